# Fig 5.10 (Example 5.8): a feedback controller.  The bigActor at uav0 observes what is
# beside its host and requests MOVE_HOST_TO(oilSpill0) only when it has just seen
# oilSpill0 there.  Alone, served first come first served, from η = μ = ∅: Theorem 3.2's
# hypotheses.
system fig5_10_feedback;
model "fig4_17_oil_spill.bgm";
bigraph { searchArea0:Loc.(uav0:Uav[3G,ais0] | oilSpill0:Loc) | airfield:Loc }
locality HOST, CHILDREN(HOST), CHILDREN(PARENT(HOST));

bigactor controller hosted_at uav0 {
  loop {
    observe(CHILDREN(PARENT(HOST)));
    receive obs {
      case contains(obs, oilSpill0) => control(MOVE_HOST_TO(oilSpill0));
      case _ => {}
    }
  }
}
