#pragma once
// The low-level API's motors and passive joints in its order (Agility's DigitMotors and
// DigitJoints, the facts sheet §4-§5): the name of each in Agility's stream (ARTL field prefix)
// and in Digit's MJCF. Header-only: the backend and the stand-in both use it.

#include <array>

namespace lipwalk::hardware {

inline constexpr int kLlapiMotorCount = 20;
inline constexpr int kLlapiJointCount = 10;

struct LlapiChannelName {
  const char* llapi;  // "left_hip_roll"
  const char* mjcf;   // "left-leg/hip-roll"
};

inline const std::array<LlapiChannelName, kLlapiMotorCount>& LlapiMotorNames() {
  static constexpr std::array<LlapiChannelName, kLlapiMotorCount> names = {{
      {"left_hip_roll", "left-leg/hip-roll"},
      {"left_hip_yaw", "left-leg/hip-yaw"},
      {"left_hip_pitch", "left-leg/hip-pitch"},
      {"left_knee", "left-leg/knee"},
      {"left_toe_A", "left-leg/toe-a"},
      {"left_toe_B", "left-leg/toe-b"},
      {"right_hip_roll", "right-leg/hip-roll"},
      {"right_hip_yaw", "right-leg/hip-yaw"},
      {"right_hip_pitch", "right-leg/hip-pitch"},
      {"right_knee", "right-leg/knee"},
      {"right_toe_A", "right-leg/toe-a"},
      {"right_toe_B", "right-leg/toe-b"},
      {"left_shoulder_roll", "left-arm/shoulder-roll"},
      {"left_shoulder_pitch", "left-arm/shoulder-pitch"},
      {"left_shoulder_yaw", "left-arm/shoulder-yaw"},
      {"left_elbow", "left-arm/elbow"},
      {"right_shoulder_roll", "right-arm/shoulder-roll"},
      {"right_shoulder_pitch", "right-arm/shoulder-pitch"},
      {"right_shoulder_yaw", "right-arm/shoulder-yaw"},
      {"right_elbow", "right-arm/elbow"},
  }};
  return names;
}

inline const std::array<LlapiChannelName, kLlapiJointCount>& LlapiJointNames() {
  // The heel spring is last in the LLAPI's order (the MJCF tree has it third).
  static constexpr std::array<LlapiChannelName, kLlapiJointCount> names = {{
      {"left_shin", "left-leg/shin"},
      {"left_tarsus", "left-leg/tarsus"},
      {"left_toe_pitch", "left-leg/toe-pitch"},
      {"left_toe_roll", "left-leg/toe-roll"},
      {"left_heel_spring", "left-leg/heel-spring"},
      {"right_shin", "right-leg/shin"},
      {"right_tarsus", "right-leg/tarsus"},
      {"right_toe_pitch", "right-leg/toe-pitch"},
      {"right_toe_roll", "right-leg/toe-roll"},
      {"right_heel_spring", "right-leg/heel-spring"},
  }};
  return names;
}

}  // namespace lipwalk::hardware
