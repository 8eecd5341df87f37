# Two feedback grabbers in one room, racing for the same tokens (Example 3.11 made
# feedback).  Under atomic read-write (Def 3.13) and FCFS, Theorem 3.3 says every
# reachable configuration is safe.  They are not partitioned (their areas of
# influence share the tokens), so Theorem 3.4 does not apply.
system thm3_3_grabbers;
model "fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | bag1:Bag | t0:Token | t1:Token) }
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
