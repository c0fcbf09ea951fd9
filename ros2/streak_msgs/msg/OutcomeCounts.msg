# OutcomeCounts: generated from idl/score.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).
# Counts of one lookahead (horizon (lookahead + 1) dt), over evaluated nodes and scored ticks.

uint64 n_moved_correct  # both moved, same destination
uint64 n_moved_wrong  # both moved, different destination
uint64 n_moved_missed  # truth moved, prediction did not
uint64 n_unmoved_wrong  # prediction moved, truth did not
uint64 n_unmoved_correct  # neither moved
