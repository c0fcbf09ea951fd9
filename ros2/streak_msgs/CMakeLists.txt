# SPDX-License-Identifier: Apache-2.0
# streak_msgs: the ROS 2 messages of the STREAK pipeline's topics, for colcon. The .msg files are
# generated from the project's IDL (python3 ros2/idl_to_msg.py --out ros2/streak_msgs/msg idl/*.idl)
# and the project's ctest ros2_msgs_match_idl fails when they, or this list, differ from it. With
# the services' --naming ros2, `ros2 topic echo /streak/predict/relocations` then works.
cmake_minimum_required(VERSION 3.8)
project(streak_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/DayScore.msg"
  "msg/GraphDelta.msg"
  "msg/GraphState.msg"
  "msg/ModelSnapshot.msg"
  "msg/NodeChange.msg"
  "msg/ObjectRelocation.msg"
  "msg/Observation.msg"
  "msg/OutcomeCounts.msg"
  "msg/PredictionRequest.msg"
  "msg/Reject.msg"
  "msg/RelocationPrediction.msg"
  "msg/RobotClock.msg"
  "msg/RobotObservation.msg"
  "msg/SampleFeature.msg"
  "msg/SampleFeatures.msg"
  "msg/ServiceStatus.msg"
  "msg/SessionEvent.msg"
  "msg/StreamPosition.msg"
  "msg/TrainingProgress.msg"
  "msg/TrainingSample.msg"
  "msg/TrainingSet.msg"
  "msg/UnauthenticatedPeer.msg"
  "msg/WeightedSample.msg"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
