# Two grabbers in two rooms, each grabbing the token it sees.  Each changes what it
# observes itself, never what the other observes: no back-channel (§3.5), in every
# interleaving — so what a step changes is compared with what the other saw in the
# configuration the step leaves, not in an older one.
system two_rooms;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room0:Room.(bag0:Bag | t0:Token) | room1:Room.(bag1:Bag | t1:Token) }
locality HOST, CHILDREN(PARENT(HOST));

def grab_what_you_see() {
  observe(CHILDREN(PARENT(HOST)));
  ready(obs);
  tokens = nodes(obs, Token);
  if !empty(tokens) {
    control(GRAB(first(tokens)));
  }
}

bigactor grabber0 hosted_at bag0 { grab_what_you_see(); }
bigactor grabber1 hosted_at bag1 { grab_what_you_see(); }
