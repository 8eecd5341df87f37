# Example 4.2 (§4.5, Figs 4.17-4.25): the oil-spill monitoring mission.  The operator's
# bigActor at emsaHQ looks at what is linked to it, and sends the first UAV to track
# oil spills (Fig 4.22) and to listen to AIS (Fig 4.24); at each spill the tracker
# sends a sampler to the vessel (Fig 4.23), which deploys its AUV, samples, collects.
# The environment is a bigActor too (§4.5), using the rules of Fig 4.20.
#
# The bigraph is Fig 4.17's at the start of the timeline of Fig 4.25: the UAVs at the
# airfield, each AUV aboard its vessel, uav0 not yet receiving tanker0's AIS.
system ex4_2_oil_spill;
model "fig4_17_oil_spill.bgm";
bigraph {
  searchArea:Loc.(tanker0:Tanker[ais0] | spill0:Loc | vessel0:Vessel[3G,a0].auv0:Auv[a0])
  | shore:Loc.vessel1:Vessel[3G,a1].auv1:Auv[a1]
  | airfield:Loc.(uav0:Uav[3G,ais1] | uav1:Uav[3G,ais3])
  | emsaHQ:HQ[3G,ais2]
}
locality HOST, CHILDREN(HOST), CHILDREN(PARENT(HOST));

def track_oilSpills(vessel) {
  control(MOVE_HOST_TO(searchArea));
  loop {
    observe(CHILDREN(PARENT(HOST)));
    ready(obs);
    for spill in nodes(obs, Loc) {
      control(MOVE_HOST_TO(spill));
      spawn at vessel { sample_spill(spill); }
    }
  }
}

def sample_spill(spill) {
  observe(CHILDREN(HOST));
  ready(obs);
  auvs = nodes(obs, Auv);
  if !empty(auvs) {
    control(DEPLOY(first(auvs)));
    control(SAMPLE(first(auvs), spill));
    control(COLLECT(first(auvs)));
  } else {
    print("Not enough resources.");
  }
}

def ais_receiver(rcv) {
  loop {
    observe(LINKED_TO(HOST));
    ready(obs);
    tankers = nodes(obs, Tanker);
    if !empty(tankers) {
      send(rcv, tankers);
    }
  }
}

bigactor emsa hosted_at emsaHQ with log = [] {
  observe(LINKED_TO(HOST));
  ready(obs);
  uavs = nodes(obs, Uav);
  vessels = nodes(obs, Vessel);
  if !empty(uavs) && !empty(vessels) {
    me = self;
    spawn at first(uavs) { track_oilSpills(first(vessels)); }
    spawn at first(uavs) { ais_receiver(me); }
    loop {
      ready(msg);
      log = msg :: log;
    }
  } else {
    print("Not enough resources.");
  }
}

# The environment: uav0 comes within range of tanker0's AIS.
bigactor env hosted_at searchArea locality everywhere {
  control(CONNECT_TO(ais0, uav0));
}
