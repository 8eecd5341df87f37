# Example 3.4 as Fig 3.10 prints it: app is "hosted_at smartphone", and the prose says
# "app is hosted at the bigraph node smartphone"; Fig 2.3's bigraph, which the example
# uses, names that node sp (paper_examples/ex3_4_app_social.bas).  As printed, the
# system has no initial configuration.
system ex3_4_fig3_10;
model "../../fig2_3_city.bgm";

bigactor app hosted_at smartphone {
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
