# Two feedback grabbers in one room, each grabbing once what it sees: both may see t0,
# both ask for it, one gets it and the other's request waits for ever once both have
# ended (Def 3.10: not safe).  Atomic read-write (Def 3.13, strictly) forbids the
# interleaving, a single bigActor (Thm 3.2) or partitioning (Thm 3.4) excludes the
# system: each hypothesis is what stands between this system and the unsafe state.
system race_once;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | bag1:Bag | t0:Token | t1:Token) }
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
