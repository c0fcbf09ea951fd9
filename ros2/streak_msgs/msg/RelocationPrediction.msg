# RelocationPrediction: generated from idl/prediction.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

string household
uint64 request_id  # 0 for a prediction on a graph-state tick
uint8 split
int32 day
uint32 tick
float64 time_min
uint32 model_version
ObjectRelocation[] relocations
