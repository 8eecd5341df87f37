# Three UAVs on the shore, each sent to its own search area: more than 500 states, where
# an exploration of Theorems 5.3 and 5.4 reports its progress.
system three_uavs;
semantics logical-space;
model "../../paper_examples/fig4_17_oil_spill.bgm";
bigraph { shore:Loc.(uav0:Uav[3G,ais0] | uav1:Uav[3G,ais1] | uav2:Uav[3G,ais2]) | searchArea0:Loc | searchArea1:Loc | searchArea2:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  searchArea1: polygon (36.04, -8.59), (36.04, -8.79), (35.94, -8.79), (35.94, -8.59);
  searchArea2: polygon (35.04, -8.59), (35.04, -8.79), (34.94, -8.79), (34.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
  uav1: point (37.14, -8.59);
  uav2: point (37.13, -8.60);
}

bigactor first hosted_at uav0 { observe(HOST); ready(h); control(MOVE_HOST_TO(searchArea0)); observe(HOST); ready(g); }
bigactor second hosted_at uav1 { observe(HOST); ready(h); control(MOVE_HOST_TO(searchArea1)); observe(HOST); ready(g); }
bigactor third hosted_at uav2 { observe(HOST); ready(h); control(MOVE_HOST_TO(searchArea2)); observe(HOST); ready(g); }
