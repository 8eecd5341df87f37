# Two UAVs: the first has two observations pending, their READYs taken by ⟨rcv_obs⟩
# (Eq 5.6), which removes a request from η without serving it; FCFS (Def 3.4) must
# keep its flags in line with η through such steps.
system two_readies;
semantics logical-space;
model "../../paper_examples/fig4_17_oil_spill.bgm";
bigraph { shore:Loc.(uav0:Uav[3G,ais0] | uav1:Uav[3G,ais1]) | searchArea0:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
  uav1: point (37.14, -8.59);
}
bigactor first hosted_at uav0 { observe(HOST); observe(PARENT(HOST)); ready(o); ready(p); control(MOVE_HOST_TO(searchArea0)); }
bigactor second hosted_at uav1 { control(MOVE_HOST_TO(searchArea0)); observe(HOST); ready(o); }
