# SessionEvent: generated from idl/session.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

# enum SessionEventKind (IDL), written as uint32 like an XCDR1 enum
uint32 SESSION_BEGIN=0
uint32 DAY_BEGIN=1
uint32 DAY_END=2
uint32 SESSION_END=3
uint32 TRAIN_END=4
uint32 TIME_ADVANCE=5

string household
int32 session  # learning session k (households in order D_0 .. D_k)
uint32 kind  # SessionEventKind: SESSION_BEGIN, DAY_BEGIN, DAY_END, SESSION_END, TRAIN_END, TIME_ADVANCE
uint8 split  # 0 train, 1 test (DAY_* events)
int32 day
float64 first_time_min
float64 last_time_min
uint64 seq  # own position in the producer's stream
uint64 last_seq  # seq of the last item this event closes
uint32 n_items  # items (observations or samples) the event closes
uint32 n_train_days  # SESSION_* events: days per split
uint32 n_test_days
