# Fig 4.26: broadcast(msg) sends msg to every bigActor hosted at a node linked to the
# host, found with HOSTED_AT(LINKED_TO(HOST)) (§4.6) -- no address is passed around.
# The robots of Fig 3.1 share wifi; robot3, in building1 too, is on another network.
system fig4_26_broadcast;
model "fig3_1_robots.bgm";
bigraph {
  building0:Building.(room0:Room.robot0:Robot[wifi] | room1:Room.robot1:Robot[wifi])
  | building1:Building.(robot2:Robot[wifi] | robot3:Robot[lan])
}

def broadcast(msg) {
  observe(HOSTED_AT(LINKED_TO(HOST)));
  ready(obs);
  for b in obs {
    send(b, msg);
  }
}

bigactor caller hosted_at robot0 {
  broadcast("gather");
}

bigactor l1 hosted_at robot1 { ready(m); }
bigactor l2 hosted_at robot2 { ready(m); }
bigactor l3 hosted_at robot3 { ready(m); }
