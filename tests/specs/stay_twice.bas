# stay_ashore.bas with a second request no execution actuates: MOVE_HOST_TO(uav0), uav0 no
# location: Thm 5.3 names both missing trajectories (and MOVE_HOST_TO(shore) as in stay_ashore).
system stay_twice;
semantics logical-space;
model "../../paper_examples/fig4_17_oil_spill.bgm";
bigraph { shore:Loc.uav0:Uav[3G,ais0] | searchArea0:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
}

bigactor uav hosted_at uav0 { control(MOVE_HOST_TO(uav0)); control(MOVE_HOST_TO(shore)); }
