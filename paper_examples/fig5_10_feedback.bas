# Fig 5.10 (Example 5.8): a feedback controller, a spatial agent.  The agent at uav0
# observes what is beside its host and requests MOVE_HOST_TO(oilSpill0) only when it has
# just seen oilSpill0 there.  Coordinates as in Example 5.3 (the spill's polygon is
# ex5_4_oil_spill.bas's).  Its BigActor-semantics counterpart, for Theorem 3.2, is
# thm3_2_feedback.bas.
system fig5_10_feedback;
semantics logical-space;
model "fig4_17_oil_spill.bgm";
bigraph { searchArea0:Loc.(uav0:Uav[3G,ais0] | oilSpill0:Loc) | shore:Loc }

physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  oilSpill0: polygon (36.99, -8.63), (36.98, -8.60), (36.96, -8.61), (36.96, -8.66), (36.99, -8.67);
  uav0: point (37.01, -8.62);
}

bigactor controller hosted_at uav0 {
  loop {
    observe(CHILDREN(PARENT(HOST)));
    receive obs {
      case contains(obs, oilSpill0) => control(MOVE_HOST_TO(oilSpill0));
      case _ => {}
    }
  }
}
