# The grabbers of thm3_3_open_window.bas with the locality the thesis gives its
# grabbers (HOST, CHILDREN(PARENT(HOST)), D4).  Def 3.12(3) asks each control request
# to be executable in ⟨α | ∅ | {r} | B_obs⟩: in the observed bigraph B_obs the host is
# a root, PARENT(HOST) is undefined there, so local(R) never holds and no grabber is
# feedback — every execution leaves the hypotheses of Theorems 3.2–3.4, which then say
# nothing of it.  Read on the bigraph B_obs was observed in (feedback = whole), the
# same system breaks Theorem 3.3.
system def3_12_locality;
model "../fig3_20_tokens.bgm";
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
