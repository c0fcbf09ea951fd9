# GraphState: generated from idl/graph.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

string household
int32 session
uint8 split
int32 day
uint32 tick
float64 time_min
uint64 seq  # position in the graph service's state stream (all households)
int16[] parent  # N entries, -1 for roots
bool day_end  # the day's last tick: no sample follows it (streak-predict closes the day's online score on it)
