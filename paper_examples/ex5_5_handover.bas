# Example 5.5 (Fig 5.6): handing control of uav0 over from Alice's station csA to Bob's,
# csB, aboard a vessel.  The channels are connections: ch0 joins csA and the UAV; ch1,
# csB's, has no physical interpretation until Bob turns it on.  Alice switches the UAV
# to channel 1 (it leaves ch0, then joins ch1); if the UAV does not come up on channel 1,
# it returns to channel 0 by itself.  These are environment events (D14): they change the
# physical model only.  Logically the UAV stays on ch0 until Bob's station observes it on
# ch1 (⟨sense⟩ takes the link from P, D12), and Bob then declares the hand-over done.
# The thesis gives no coordinates for this example: these put csA ashore, the UAV and
# the vessel in Example 5.3's search area.
system ex5_5_handover;
semantics logical-space;
model {
  %active Loc : 0; %active Uav : 1; %active CS : 1;
  %rule MOVE_HOST_TO(loc) HOST.$0 || loc.$1 -> nil || loc.(HOST.$0 | $1);
  nil;
}
bigraph { shore:Loc.csA:CS[ch0] | searchArea0:Loc.(uav0:Uav[ch0] | csB:CS[ch1]) }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  csA: point (37.14, -8.58);
  csB: point (36.96, -8.75);
  uav0: point (37.01, -8.62);
  connection ch0: csA, uav0;
}

environment {
  bob_listens: connect ch1: csB;
  alice_switches: connect ch0: csA;
  uav_on_channel1: connect ch1: csB, uav0;
  timeout: connect ch0: csA, uav0;
}

bigactor bob hosted_at csB with seen = false {
  while !seen {
    observe(LINKED_TO(HOST));
    ready(linked);
    seen = contains(linked, uav0);
  }
  print("handover successful");
}
