# Example 5.6 (Fig 5.7): an inconsistent structure.  The logical model has uav0 in
# shore; physically it is in the search area (Example 5.3's coordinates, the UAV where
# Table 5.1 has it at t3).  `bigactor show` reports the inconsistency (Def 5.4); an
# observation of what is beside the UAV (as P says: the search area's children) brings L
# in line with P for what it sees (D12).
system ex5_6_inconsistent;
semantics logical-space;
model "fig4_17_oil_spill.bgm";
bigraph { shore:Loc.uav0:Uav[3G,ais0] | searchArea0:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (36.97, -8.64);
}

bigactor uav hosted_at uav0 {
  observe(CHILDREN(PARENT(HOST)));
  ready(where);
}
