# UnauthenticatedPeer: generated from idl/status.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).
# With DDS Security: a participant that announced a certificate of the CA's form and has not
# completed authentication with this service (so nothing flows between them yet).

string participant  # its GUID prefix, as Fast DDS prints it
string name  # the participant name it announces ("streak-train")
string role  # the role of the certificate subject it announces
uint64 waiting_ms  # since it was discovered
string topics  # this service's topics that role writes or reads
