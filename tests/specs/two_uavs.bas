# Two UAVs on the shore, both sent to the search area: their control requests touch the
# same names of L (searchArea0), so they do not follow a partitioning control (Def 5.15).
system two_uavs;
semantics logical-space;
model "../../paper_examples/fig4_17_oil_spill.bgm";
bigraph { shore:Loc.(uav0:Uav[3G,ais0] | uav1:Uav[3G,ais1]) | searchArea0:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
  uav1: point (37.14, -8.59);
}

bigactor first hosted_at uav0 { control(MOVE_HOST_TO(searchArea0)); }
bigactor second hosted_at uav1 { control(MOVE_HOST_TO(searchArea0)); }
