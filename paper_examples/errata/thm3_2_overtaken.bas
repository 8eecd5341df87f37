# A single feedback bigActor whose two requests Def 3.4, as written, lets the second
# serve first: the observation it makes in between overtakes the first PACK, so the
# first may never be served (λi ≺t λj ⇒ schd(λi) ≺t schd(λj) constrains only requests
# that are both served).  The second PACK takes the only Box, the first then waits for
# ever: a configuration with η ≠ ∅ where no rule applies, within every hypothesis of
# Theorems 3.2, 3.3 and 3.4 under the thesis's words.
system thm3_2_overtaken;
model {
  %active Room : 0; %active Bot : 1; %active Box : 0; %name w;
  %rule PACK HOST.$0 | Box -> HOST.($0 | Box);
  r0:Room.(b0:Bot[w] | Box);
}

bigactor packer hosted_at b0 {
  observe(CHILDREN(PARENT(HOST)));
  ready(first);
  control(PACK);
  observe(CHILDREN(PARENT(HOST)));
  ready(second);
  control(PACK);
  ready(done);
}
