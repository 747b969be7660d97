"""Nothing leaks over 1000 short Simulation objects (each built, stepped, logged, finished or
dropped): the resident memory after them is within a small fraction of what the Simulations
would hold had they not been freed."""

import ctypes
import gc
import os

import lipwalk

CONFIG = {"sim.duration_s": 0.05}


def rss_bytes():
    """Resident memory after the garbage collector and malloc_trim (memory freed but kept by
    the allocator would otherwise hide or fake a leak)."""
    gc.collect()
    ctypes.CDLL("libc.so.6").malloc_trim(0)
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def use_one(k):
    sim = lipwalk.Simulation(config)
    sim.step(0.01)
    sim.set_command(0.1, 0.0, 0.0)
    sim.push([0.0, 5.0, 0.0], 0.005)
    sim.step(0.01)
    sim.log()
    if k % 2 == 0:
        sim.finish()  # and half of them dropped unfinished
    if k % 5 == 0:
        sim.reset(seed=k)


config = lipwalk.load_config(None, CONFIG)


def test_no_leak_over_1000_simulations():
    for k in range(50):  # warm-up: first-use allocations (schemas, MuJoCo, numpy, caches)
        use_one(k)
    before = rss_bytes()
    # What one live Simulation costs: 20 kept alive at once.
    held = [lipwalk.Simulation(config) for _ in range(20)]
    for sim in held:
        sim.step(0.01)
    per_simulation = max((rss_bytes() - before) / len(held), 1.0)
    del held, sim
    for k in range(50):
        use_one(k)
    start = rss_bytes()
    for k in range(1000):
        use_one(k)
    growth = rss_bytes() - start
    # Bound: 2 Simulations' worth for 1000 of them (~18 kB each, where one holds ~9 MB): a leaked
    # model, session or log fails, and so does a few kB per object (a state dict, a log array);
    # heap fragmentation after malloc_trim is far below that (measured: ~0.01 MB in all).
    assert growth < 2 * per_simulation, (
        f"RSS grew {growth / 1e6:.1f} MB over 1000 Simulations; one holds "
        f"{per_simulation / 1e6:.2f} MB")
    print(f"one Simulation ~{per_simulation / 1e6:.2f} MB; growth over 1000: {growth / 1e6:.2f} MB")
