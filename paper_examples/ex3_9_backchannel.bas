# Example 3.9: a at the smartphone and a' at the server may use MOVE_HOST_TO and
# CONNECT_HOST_TO and observe with HOST, PARENT(HOST) and CHILDREN(PARENT(HOST)); only
# a migrates.  a can move to any street but street5 and connect to any hotspot but
# wlan2; a' observes only srv and wlan2.  The reachable areas are disjoint: by
# Theorem 3.1 there is no back-channelling.
system ex3_9_backchannel;
model "fig2_3_city.bgm";

bigactor a hosted_at sp {
  observe(HOST); ready(here);
  observe(PARENT(HOST)); ready(street);
  observe(CHILDREN(PARENT(HOST))); ready(around);
  control(MOVE_HOST_TO(street3));
  control(CONNECT_HOST_TO(wlan0));
  migrate(srv);
}

bigactor a2 hosted_at srv {
  loop {
    observe(HOST); ready(here);
    observe(PARENT(HOST)); ready(up);
    observe(CHILDREN(PARENT(HOST))); ready(around);
    if false {
      control(MOVE_HOST_TO(street5));
      control(CONNECT_HOST_TO(wlan2));
    }
  }
}
