# SampleFeatures: generated from idl/model.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).
# The features of a session's whole training set under the model trained on it, in chunks.

int32 session  # session whose model computed the features
uint32 chunk  # 0 .. n_chunks - 1
uint32 n_chunks
uint32 n_features  # in all chunks
SampleFeature[] features
