# RobotObservation: generated from idl/observation.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).
# From stamp_s on, object_id is INSIDE/ON location_id. A robot reports an object when it sees it
# somewhere new; its first reports in a household must place every object of it.

# enum Relation (IDL), written as uint32 like an XCDR1 enum
uint32 RELATION_INSIDE=0
uint32 RELATION_ON=1

string household  # where the robot is (the context); a new name starts a new one
uint64 seq  # the robot's count of observations published, this one included
float64 stamp_s  # robot clock: seconds since 1970-01-01 00:00 UTC
int32 object_id
uint32 relation  # Relation: RELATION_INSIDE, RELATION_ON
int32 location_id
