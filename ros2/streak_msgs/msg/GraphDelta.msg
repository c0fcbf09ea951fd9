# GraphDelta: generated from idl/graph.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

string household
int32 session
uint8 split
int32 day
uint32 tick  # grid step within the day
float64 time_min  # grid time t
uint64 seq  # position in the graph service's stream
NodeChange[] changes  # nodes whose parent changed since the previous tick
