# TrainingProgress: generated from idl/model.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

int32 session
uint32 epoch
uint32 n_epochs
uint32 n_samples
float64 loss
float64 elapsed_seconds
float64 eta_seconds
string state  # "queued", "training", "fisher", "done"
