# ServiceStatus: generated from idl/status.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

# enum ServiceState (IDL), written as uint32 like an XCDR1 enum
uint32 STATE_STARTING=0
uint32 STATE_RUNNING=1
uint32 STATE_BUSY=2
uint32 STATE_IDLE=3
uint32 STATE_STOPPING=4

string service  # "ingest", "graph", "train", "buffer", "predict"
uint32 state  # ServiceState: STATE_STARTING, STATE_RUNNING, STATE_BUSY, STATE_IDLE, STATE_STOPPING
uint64 uptime_ms
uint64 n_received
uint64 n_published
uint64 n_rejected
string detail
string participant  # this service's GUID prefix
UnauthenticatedPeer[] unauthenticated_peers
