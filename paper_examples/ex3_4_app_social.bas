# Example 3.4 (Fig 3.10): app, at the smartphone, observes the nodes linked to its host;
# when the server is among them it sends the status update, otherwise it moves to
# street3 and connects to wlan0, and tries again.
system ex3_4_app_social;
model "fig2_3_city.bgm";

bigactor app hosted_at sp {
  loop {
    observe(LINKED_TO(HOST));
    receive obs {
      case contains(obs, srv) => send(social, ("Nina", "Feeling good"));
      case _ => {
        control(MOVE_HOST_TO(street3));
        control(CONNECT_HOST_TO(wlan0));
      }
    }
  }
}

bigactor social hosted_at srv with statusMap = {"Nina": "Put a spell on you", "Miles": "Kind of Blue"} {
  ready(x);
  statusMap = put(statusMap, x[0], x[1]);
}
