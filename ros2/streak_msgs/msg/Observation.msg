# Observation: generated from idl/observation.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

# enum Split (IDL), written as uint32 like an XCDR1 enum
uint32 SPLIT_TRAIN=0
uint32 SPLIT_TEST=1

# enum Relation (IDL), written as uint32 like an XCDR1 enum
uint32 RELATION_INSIDE=0
uint32 RELATION_ON=1

string household  # household name, e.g. "household0"
uint64 seq  # position in the ingest's stream (shared with SessionEvent)
uint32 split  # Split: SPLIT_TRAIN, SPLIT_TEST
int32 day  # day number within the split
float64 time_min  # minutes since midnight of the day (may exceed 1440)
int32 object_id
uint32 relation  # Relation: RELATION_INSIDE, RELATION_ON
int32 location_id
