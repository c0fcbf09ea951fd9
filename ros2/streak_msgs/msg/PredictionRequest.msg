# PredictionRequest: generated from idl/prediction.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

string household
uint64 request_id
float64 time_min
uint32 n_steps  # rollout steps of dt (1 .. 12)
int16[] parent  # current state, N entries
