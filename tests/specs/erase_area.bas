# Example 5.4 with an environment that may erase the search area (Def 5.14: obtrusive
# while the UAV's request to go there is pending): for the golden reports of Thms 5.3, 5.4.
#
system erase_area;
semantics logical-space;
model "../../paper_examples/fig4_17_oil_spill.bgm";
bigraph { shore:Loc.uav0:Uav[3G,ais0] | searchArea0:Loc.oilSpill0:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
}

environment {
  erase: remove searchArea0;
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
