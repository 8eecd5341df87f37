# Two feedback grabbers, each grabbing once a token it sees.  Def 3.13 constrains the
# window from an ⟨obs⟩ of a to a's next ⟨ctr⟩/⟨mgrt⟩/⟨snd⟩ only once that serve exists
# ("k = min{…}"): a window that never closes constrains nothing.  grabber1's GRAB
# takes t0 while grabber0's window on t0 is open; grabber0's GRAB(t0) then waits for
# ever — unsafe (Def 3.10) within every hypothesis of Theorem 3.3, as written.  No
# locality constraint, so that Def 3.12(3) on the observed bigraph can hold.
system thm3_3_open_window;
model "../fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | bag1:Bag | t0:Token | t1:Token) }
locality everywhere;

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
