# Example 3.9 (ex3_9_backchannel.bas) with a third bigActor at the server that only
# observes, for ever: more than 500 states under the hypotheses of Theorems 3.2-3.4,
# where an exploration reports its progress.
system three_observers;
model "../../paper_examples/fig2_3_city.bgm";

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

bigactor a3 hosted_at srv {
  loop {
    observe(HOST); ready(h3);
    observe(PARENT(HOST)); ready(p3);
  }
}
