# RobotClock: generated from idl/observation.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).
# The robot's clock, like ROS 2's /clock: ingest closes days and advances grid ticks on it
# between observations (a simulator runs it at F x real time). DDS does not order samples across
# topics, so a tick names the last observation published before it: ingest holds the tick until
# that one is in (0: nothing to wait for).

float64 stamp_s  # seconds since 1970-01-01 00:00 UTC
uint64 last_seq  # RobotObservation.seq of the robot's last observation before it
