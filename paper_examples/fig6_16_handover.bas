# Fig 6.16: the bigActor at ground station gcs2 shows what is linked to its host and
# hands uav0 over to gcs0 on "handover", to gcs1 on "emergency".  The thesis's
# `case obs: Observation` is a test of the message's kind; `display` is print.  The
# operator's graphical interface, which sent those messages, is a bigActor here.
system fig6_16_handover;
model "fig6_13_handover.bgm";
locality HOST, LINKED_TO(HOST);

bigactor station hosted_at gcs2 {
  observe(LINKED_TO(HOST));
  loop {
    receive msg {
      case kind(msg) == "observation" => {
        print(msg);
        observe(LINKED_TO(HOST));
      }
      case msg == "handover" => control(HANDOVER(uav0, gcs0));
      case msg == "emergency" => control(HANDOVER(uav0, gcs1));
    }
  }
}

bigactor gui hosted_at gcs2 {
  send(station, "handover");
  send(station, "emergency");
}
