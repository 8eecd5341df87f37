# Two feedback grabbers, each in its own room with its own tokens: their areas of
# influence (and links) are disjoint at all times (Def 3.14), and Theorem 3.4 says every
# reachable configuration is safe under FCFS.
system thm3_4_grabbers;
model "fig3_20_tokens.bgm";
bigraph { room0:Room.(bag0:Bag | t0:Token) | room1:Room.(bag1:Bag | t1:Token | t2:Token) }
locality HOST, CHILDREN(PARENT(HOST));

def grab_what_you_see() {
  loop {
    observe(CHILDREN(PARENT(HOST)));
    ready(obs);
    tokens = nodes(obs, Token);
    if !empty(tokens) {
      control(GRAB(first(tokens)));
    }
  }
}

bigactor grabber0 hosted_at bag0 { grab_what_you_see(); }
bigactor grabber1 hosted_at bag1 { grab_what_you_see(); }
