# *Smartphone* over smartphone.bgm: the thesis's Example 3.5 as the original runtime ran
# it (its CONNECT_HOST_TO joins the host to wlan0's link, wherever the host is).
system smartphone;
model "../../tests/corpus/bars-scala/smartphone.bgm";
rules bars;

bigactor app hosted_at sp {
  control(MOVE_HOST_TO(street1));
  observe(CHILDREN(PARENT(HOST)));
  ready(photo);
  control(MOVE_HOST_TO(street3));
  control(CONNECT_HOST_TO(wlan0));
  send(server, photo);
}

bigactor server hosted_at srv with log = [] {
  ready(photo);
  log = photo :: log;
}
