# Example 3.5 (Fig 3.14): app2, hosted at the smartphone sp, moves to street1, takes a
# photo of the street (the observation CHILDREN(PARENT(HOST))), moves to street3,
# connects to wlan0 and sends the photo to social2, hosted at the server srv.
system ex3_5_app2_social2;
model "fig2_3_city.bgm";

bigactor app2 hosted_at sp {
  control(MOVE_HOST_TO(street1));
  observe(CHILDREN(PARENT(HOST)));
  ready(photo);
  control(MOVE_HOST_TO(street3));
  control(CONNECT_HOST_TO(wlan0));
  send(social2, photo);
}

bigactor social2 hosted_at srv with log = [] {
  ready(photo);
  log = photo :: log;
}

# Example 2.3's sorting Σcity (WiFi is the city's Wlan; the server, inside a hotspot,
# is a device like the phone).
sorting {
  Street: s; Wlan: w; Smart, Server: p; Building: b;
  atomic p;
  children s: w, p, b;
  children b: p, w;
  children w: p;
  roots s;
}
