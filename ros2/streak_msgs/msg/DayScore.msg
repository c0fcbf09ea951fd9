# DayScore: generated from idl/score.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).
# Published when a day is closed: one per model version that answered ticks of the day.

string household
int32 session
uint8 split  # 0 train, 1 test (live mode: 0, every day is learned from)
int32 day
uint32 model_version  # 0: before any model
uint32 n_ticks  # predictions of this version scored on the day
OutcomeCounts[] by_lookahead  # L entries: lookahead 0 (10 min) .. L-1 (120 min)
