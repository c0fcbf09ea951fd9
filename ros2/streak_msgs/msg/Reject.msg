# Reject: generated from idl/status.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

string service
string topic  # where the bad input came from
string source  # file:line, sample seq, ...
string reason
uint64 n_rejected  # running count in that service
