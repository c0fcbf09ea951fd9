# ObjectRelocation: generated from idl/prediction.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

int32 node  # vocabulary index
int32 object_id  # dataset node id
int32 from_node
int32 to_node
float32 probability
uint32 step  # first rollout step with the move (0 = within dt)
float32 minutes_ahead  # (step + 1) dt
