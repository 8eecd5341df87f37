# Fig 6.15: the UAV's logical-space program in the field test.  It moves to the search
# area, observes, and moves onto oilSpill0 when it sees it (the oil spill appears
# when the environment, a bigActor here, creates it: NEW_OIL of Fig 4.20).
#
# The figure's `Thread.sleep(60000)` at the end of each round is left out: time is not
# part of the semantics (Fig 3.13 has no clock), so a pause changes no execution.  As
# the figure writes it, only the `case _` branch observes again: once the UAV has moved,
# its next `react` waits for an observation nobody requested (the runtime's periodic
# loop is not in the program), and the configuration is terminal (Def 3.9).
system fig6_15_track;
model "fig4_17_oil_spill.bgm";
bigraph { searchArea0:Loc | airfield:Loc.uav0:Uav[3G,ais0] }
nodes oilSpill0;
locality HOST, CHILDREN(HOST), CHILDREN(PARENT(HOST));

bigactor tracker hosted_at uav0 {
  control(MOVE_HOST_TO(searchArea0));
  observe(CHILDREN(PARENT(HOST)));
  loop {
    receive obs {
      case contains(obs, oilSpill0) => control(MOVE_HOST_TO(oilSpill0));
      case _ => observe(CHILDREN(PARENT(HOST)));
    }
  }
}

# The environment stays until it sees the spill it made: an ended bigActor's requests
# are never served (D5).
bigactor env hosted_at searchArea0 locality everywhere with seen = false {
  control(NEW_OIL(oilSpill0, searchArea0));
  while !seen {
    observe(CHILDREN(HOST));
    ready(here);
    seen = contains(here, oilSpill0);
  }
}
