#ifndef LIPWALK_LLAPI_STANDIN_LOWLEVELAPI_H_
#define LIPWALK_LLAPI_STANDIN_LOWLEVELAPI_H_
/* lipwalk's own stand-in for Agility's low-level API header: the same constants, structs (field
 * order, packing) and functions as Agility's lowlevelapi.h, written from the facts in the
 * project's notes (no Agility code), so that src/hardware/llapi_robot.cc compiles unchanged
 * against either. The functions are implemented over the MuJoCo simulation of Digit v3
 * (lowlevelapi.cc); standin_control.h adds the hooks a test needs (drop the link, freeze the
 * stream, raise the error flag). SI units: N m, rad, rad/s. */

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define NUM_MOTORS 20 /* actuated joints, order of DigitMotors */
#define NUM_JOINTS 10 /* measured passive joints, order of DigitJoints */

/* The mode the robot falls back to when the client stops sending. */
typedef enum { Disabled = 0, Damping = 1, Locomotion = 2 } LLAPIOpMode;

typedef enum {
  LeftHipRoll = 0,
  LeftHipYaw,
  LeftHipPitch,
  LeftKnee,
  LeftToeA,
  LeftToeB,
  RightHipRoll,
  RightHipYaw,
  RightHipPitch,
  RightKnee,
  RightToeA,
  RightToeB,
  LeftShoulderRoll,
  LeftShoulderPitch,
  LeftShoulderYaw,
  LeftElbow,
  RightShoulderRoll,
  RightShoulderPitch,
  RightShoulderYaw,
  RightElbow
} DigitMotors;

typedef enum {
  LeftShin = 0,
  LeftTarsus,
  LeftToePitch,
  LeftToeRoll,
  LeftHeelSpring,
  RightShin,
  RightTarsus,
  RightToePitch,
  RightToeRoll,
  RightHeelSpring
} DigitJoints;

typedef struct {
  double w, x, y, z; /* scalar first */
} llapi_quaternion_t;

typedef struct {
  double time; /* s since the robot's control program started */
  bool error;  /* degraded or about to fail: the LLAPI is disabled after the shutdown delay */
  struct {
    double translation[3];
    llapi_quaternion_t orientation;
    double linear_velocity[3];
    double angular_velocity[3];
  } base; /* the robot's own estimate */
  struct {
    llapi_quaternion_t orientation;
    double angular_velocity[3];
    double linear_acceleration[3];
    double magnetic_field[3];
  } imu;
  struct {
    double position[NUM_MOTORS];
    double velocity[NUM_MOTORS];
    double torque[NUM_MOTORS];
  } motor; /* joint side */
  struct {
    double position[NUM_JOINTS];
    double velocity[NUM_JOINTS];
  } joint;
  int16_t battery_charge; /* percent */
} llapi_observation_t;

typedef struct {
  double torque_limit[NUM_MOTORS];   /* N m */
  double damping_limit[NUM_MOTORS];  /* N m s/rad */
  double velocity_limit[NUM_MOTORS]; /* rad/s */
} llapi_limits_t;

#pragma pack(push, 1)
typedef struct {
  double torque;   /* feed-forward, N m */
  double velocity; /* target, rad/s */
  double damping;  /* N m s/rad */
} llapi_motor_t;

typedef struct {
  llapi_motor_t motors[NUM_MOTORS];
  int32_t fallback_opmode; /* LLAPIOpMode */
  bool apply_command;      /* must be true for the robot to apply the command */
} llapi_command_t;
#pragma pack(pop)

void llapi_init(const char* pub_addr);
void llapi_init_custom(const char* pub_addr, int listen_port, int send_port);
void llapi_free(void);
/* 1: new data copied into obs; 0: none, obs unchanged; -1: error. */
int llapi_get_observation(llapi_observation_t* obs);
/* NULL while not connected. */
const llapi_limits_t* llapi_get_limits(void);
double llapi_get_error_shutdown_delay(void);
void llapi_send_command(llapi_command_t* cmd);
bool llapi_connected(void);

#ifdef __cplusplus
}
#endif

#endif /* LIPWALK_LLAPI_STANDIN_LOWLEVELAPI_H_ */
