# Every rule of Fig 3.13 in one short program: a trace of it has an event of each kind
# (nil fun new rcv req obs ctr mgrt snd), for the tests that falsify each trace field.
system every_rule;
model "../../paper_examples/fig2_3_city.bgm";

bigactor app hosted_at sp {
  observe(CHILDREN(PARENT(HOST)));
  ready(view);
  control(MOVE_HOST_TO(street3));
  control(CONNECT_HOST_TO(wlan0));
  migrate(srv);
  helper = new { send(social, "hi"); }
  send(social, view);
}

bigactor social hosted_at srv {
  heard = 0;
  ready(first);
  ready(second);
}
