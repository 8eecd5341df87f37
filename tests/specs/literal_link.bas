# DISCONNECT_FROM(a0, vessel0) asks for vessel0 linked to a0 — an outer name of the
# model, so matched literally: vessel0 is on a1, the redex does not occur, and the
# request is not logically executable.
system literal_link;
semantics logical-space;
model "../../paper_examples/fig4_17_oil_spill.bgm";
bigraph { shore:Loc.(vessel0:Vessel[3G,a1].auv1:Auv[a1] | auv0:Auv[a0]) }

physical {
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  vessel0: polygon (37.16, -8.60), (37.16, -8.59), (37.15, -8.59), (37.15, -8.60);
  auv1: point (37.155, -8.595);
  auv0: point (37.14, -8.58);
}

bigactor ship hosted_at vessel0 {
  control(DISCONNECT_FROM(a0, vessel0));
}
