# NodeChange: generated from idl/graph.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

int32 node  # vocabulary index
int32 old_parent  # vocabulary index, -1 for none
int32 new_parent
uint8 change_type  # 0 none, 1 leaves home, 2 other move, 3 returns home
