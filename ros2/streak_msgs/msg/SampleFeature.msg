# SampleFeature: generated from idl/model.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

int32 source_session  # the sample's key: session, day, index in day
int32 day
uint32 index_in_day
float32[] feature  # f(s), 54 values (algorithm.md section 4)
