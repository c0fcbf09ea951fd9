# ModelSnapshot: generated from idl/model.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

uint32 version  # 1 after session 0, +1 per session
int32 session
string strategy  # "streak", "finetuned", "joint"
uint32 n_nodes
uint32 hidden
float32[] parameters  # flat GTM parameter vector (common/model layout)
float64 train_seconds
