# *REP13* over REP13.bgm, the REP'13 oil-spill exercise, with the model's own rules:
# uav0 searches until it sees tanker0, reports to cs0 and returns; cs0 connects the
# vessel, which navigates to the search area and deploys its drifters; an environment
# bigActor at searchArea makes the tanker appear.
system rep13;
model "../../tests/corpus/bars-scala/REP13.bgm";

bigactor uav hosted_at u0 {
  control(search0);
  observe(CHILDREN(PARENT(HOST)));
  ready(view);
  while !contains(view, tanker0) {
    observe(CHILDREN(PARENT(HOST)));
    ready(view);
  }
  send(station, "tanker0");
  control(rth0);
}

bigactor station hosted_at cs0 {
  ready(report);
  control(connVessel0);
  send(ship, report);
}

bigactor ship hosted_at vessel0 {
  ready(order);
  control(navVessel0);
  control(deployDrifter0);
  control(deployDrifter1);
}

bigactor env hosted_at searchArea locality everywhere {
  control(genTanker0);
}
