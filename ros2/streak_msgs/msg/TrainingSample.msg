# TrainingSample: generated from idl/sample.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

string household
int32 session
uint8 split  # 0 train, 1 test
int32 day
uint32 index_in_day
uint64 seq  # position in the graph service's stream
float64 time_min  # grid time t of the target state
int16[] before  # parent vector at t - dt, N entries
int16[] after  # parent vector at t, N entries
