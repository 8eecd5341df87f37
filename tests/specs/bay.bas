# A C-shaped bay: its centroid lies in the water it encloses, outside the bay.  Sent to
# the bay, the UAV is placed at that centroid under actuate = centroid (D13), and the
# reactum premise P_R′ ⊆P P′ fails for ever; as written (actuate = exists), z3 finds a
# place in the bay (tests/test_placement.py, README "Where P′ comes from").
semantics logical-space;
model {
  %active Loc : 0; %active Uav : 0;
  %rule MOVE_HOST_TO(loc) HOST.$0 || loc.$1 -> nil || loc.(HOST.$0 | $1);
  nil;
}
bigraph { bay:Loc | shore:Loc.uav0:Uav }
physical {
  bay: polygon (0, 0), (4, 0), (4, 4), (0, 4), (0, 3), (3, 3), (3, 1), (0, 1);
  shore: polygon (10, 10), (12, 10), (12, 12), (10, 12);
  uav0: point (11, 11);
}
bigactor uav hosted_at uav0 { control(MOVE_HOST_TO(bay)); }
