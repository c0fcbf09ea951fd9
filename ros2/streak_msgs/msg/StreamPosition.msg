# StreamPosition: generated from idl/position.idl by ros2/idl_to_msg.py; do not edit (ctest ros2_msgs_match_idl).

string consumer  # "graph" (of ingest's stream), "buffer" (of the graph's samples), "predict" (of the graph's states)
uint64 run_id  # new at every start of the consumer
uint64 next_seq  # the first seq the consumer still needs
int32 session  # the consumer's learning session there (-1: none yet)
string household  # and its household ("" before the first)
