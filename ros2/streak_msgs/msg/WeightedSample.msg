# WeightedSample: generated from idl/sample.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

int32 source_session  # learning session the sample came from
int32 day  # with index_in_day: the sample's key within its session
uint32 index_in_day
float32 weight  # 1 for the new session, 1 / (beta (k - j + 1)) in memory
float64 time_min
int16[] before
int16[] after
