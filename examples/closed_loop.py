#!/usr/bin/python3
"""A closed loop in Python: every simulated second, read the robot's state and give it a new
command -- walk to a goal point on the floor, turning toward it, and stop there.

    PYTHONPATH=build/python /usr/bin/python3 examples/closed_loop.py [--quick] [--goal X Y]
"""

import argparse
import math

import lipwalk


def command_toward(state, goal):
    """A proportional walk to the goal: speed by distance, yaw rate by the bearing error."""
    dx, dy = goal[0] - state["base_x"], goal[1] - state["base_y"]
    distance = math.hypot(dx, dy)
    bearing = math.atan2(dy, dx) - state["heading"]
    bearing = math.atan2(math.sin(bearing), math.cos(bearing))
    if distance < 0.15:
        return 0.0, 0.0, 0.0
    vx = min(0.3, 0.5 * distance) * max(0.0, math.cos(bearing))
    yaw_rate = max(-0.4, min(0.4, 0.8 * bearing))
    return vx, 0.0, yaw_rate


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--goal", type=float, nargs=2, default=[2.0, 1.0], metavar=("X", "Y"))
    parser.add_argument("--quick", action="store_true", help="8 s instead of 40 s")
    args = parser.parse_args()

    duration_s = 8 if args.quick else 40
    sim = lipwalk.Simulation(None, {"sim.duration_s": duration_s, "sim.stop_at_end_s": 0,
                                    "command": "[{t_s: 0}]"})
    state = sim.step(3.0)  # stand, then step in place (gait.stand_s + gait.step_in_place_s)
    while not state["done"]:
        vx, vy, yaw_rate = command_toward(state, args.goal)
        sim.set_command(vx, vy, yaw_rate)
        state = sim.step(1.0)
        print(f"t {state['time_s']:5.1f} s  base ({state['base_x']:5.2f}, {state['base_y']:5.2f}) "
              f"heading {state['heading']:5.2f}  command vx {vx:.2f} yaw {yaw_rate:+.2f}")
    summary = sim.finish()
    print(f"{summary['steps']} steps, fell: {summary['fell']}")
    return 1 if summary["fell"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
