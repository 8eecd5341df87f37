# A UAV on the shore asked to move to the shore: MOVE_HOST_TO's redex has the host in
# another location, so no execution actuates the request (Thm 5.3's trajectory is missing).
system stay_ashore;
semantics logical-space;
model "../../paper_examples/fig4_17_oil_spill.bgm";
bigraph { shore:Loc.uav0:Uav[3G,ais0] | searchArea0:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
}

bigactor uav hosted_at uav0 { control(MOVE_HOST_TO(shore)); }
