# Fig 6.15: the UAV's logical-space program in the field test.  It moves to the search
# area, observes, and moves onto oilSpill0 when it sees it.  oilSpill0 is known to be in
# the search area (Example 5.4); its polygon appears when the spill is detected and
# georeferenced, an environment event (D14).
#
# The figure's `Thread.sleep(60000)` at the end of each round is left out: time is not
# part of the semantics, so a pause changes no execution.  As the figure writes it, only
# the `case _` branch observes again: once the UAV has moved, its next `react` waits for
# an observation nobody requested (the runtime's periodic loop is not in the program),
# and the configuration is terminal.
system fig6_15_track;
semantics logical-space;
model "fig4_17_oil_spill.bgm";
bigraph { searchArea0:Loc.oilSpill0:Loc | airfield:Loc.uav0:Uav[3G,ais0] }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  airfield: polygon (37.03, -8.95), (37.03, -8.9), (37.0, -8.9), (37.0, -8.95);
  uav0: point (37.02, -8.93);
}

environment {
  detected: add oilSpill0: polygon (36.99, -8.63), (36.98, -8.60), (36.96, -8.61), (36.96, -8.66), (36.99, -8.67);
}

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
