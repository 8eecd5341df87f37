# The logical model says the AUV auv0 is aboard vessel0; the physical model has it
# adrift beside the vessel (S is not consistent, Def 5.4).  The vessel's bigActor asks
# to deploy it: R = vessel0.auv0 is logically contained in L (R ⊆L L) while P_R is not
# physically contained in P.  Theorems 5.1 and 5.2 hold, each by a hypothesis: 5.1's "S
# is consistent", 5.2's "P_R ⊆P P".  Left out, each would be violated here.
system deploy_drifted;
semantics logical-space;
model "../../paper_examples/fig4_17_oil_spill.bgm";
bigraph { searchArea0:Loc.vessel0:Vessel[3G,a0].auv0:Auv[a0] }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  vessel0: polygon (37.00, -8.70), (37.00, -8.69), (36.99, -8.69), (36.99, -8.70);
  auv0: point (36.97, -8.64);
}

bigactor ship hosted_at vessel0 {
  control(DEPLOY(auv0));
}
