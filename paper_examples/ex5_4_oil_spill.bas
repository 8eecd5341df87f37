# Examples 5.1–5.4 (Fig 5.5, Table 5.1): the UAV uav0 leaves the shore for the search
# area, the oil spill oilSpill0 — known to be in the search area, but not where — is
# detected and georeferenced (an environment event: its polygon appears in P), the UAV
# observes it and moves onto it.  Coordinates are (latitude, longitude), Table 5.1's.
#
# Table 5.1 elides the spill's polygon ("(36.99, −8.63), (36.98, −8.60), …, (36.99, −8.67)"):
# two vertices to the south complete it.  The UAV moves to the centroid of the region
# it is sent to (D13), so it is at (36.99, −8.69) in the search area where the table has
# (37.01, −8.62): the same place for parent_P.
system ex5_4_oil_spill;
semantics logical-space;
model "fig4_17_oil_spill.bgm";
bigraph { shore:Loc.uav0:Uav[3G,ais0] | searchArea0:Loc.oilSpill0:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
}

environment {
  spill: add oilSpill0: polygon (36.99, -8.63), (36.98, -8.60), (36.96, -8.61), (36.96, -8.66), (36.99, -8.67);
}

bigactor uav hosted_at uav0 {
  control(MOVE_HOST_TO(searchArea0));
  observe(CHILDREN(PARENT(HOST)));
  ready(obs);
  if contains(obs, oilSpill0) {
    control(MOVE_HOST_TO(oilSpill0));
  }
}
