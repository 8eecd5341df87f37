# A bigActor that looks at its host, then sends to itself: `self` is its own name, hosted
# at bag0, which the observation shows, so the send is executable on it (Def 3.12 (3)).
system self_send;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room:Room.bag0:Bag }

bigactor a hosted_at bag0 {
  observe(HOST);
  ready(o);
  send(self, 0);
  ready(z);
}
