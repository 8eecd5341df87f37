# A grabber that looks only at its own bag, then grabs the token beside it.  Under the
# reading of Def 3.12(3) that Thm 3.2's proof uses (`feedback = whole`), GRAB(t0) can
# be served in the bigraph the observation was made in, but only by matching t0 (and the
# room), which the observation of HOST does not show: not feedback.
system peek_host;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | t0:Token) }
locality HOST, CHILDREN(PARENT(HOST));

bigactor grabber hosted_at bag0 {
  observe(HOST);
  ready(obs);
  control(GRAB(t0));
}
