state: done
epoch: 20
epochs: 20
eval_success: 0
eval_return: -40
wall_time_s: 702.809026574
eta_s: 0
error: ""
