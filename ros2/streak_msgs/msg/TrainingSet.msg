# TrainingSet: generated from idl/sample.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

int32 session  # the learning session this set trains
string household  # whose training days D_k are
uint32 chunk  # 0 .. n_chunks - 1
uint32 n_chunks
uint32 n_samples  # in the whole set
uint32 n_replay  # of which from the memory buffer
WeightedSample[] samples
