# The grabber sees only what shares a link with its bag: t0, not the bag itself.  Under
# `feedback = whole` (Def 3.12 (3) as Thm 3.2's proof uses it) GRAB(t0) needs no node
# but the host and t0, so the grabber is feedback although its host is not observed.
system linked_token;
model {
  %active Room : 0; %active Bag : 1; %active Token : 1;
  %rule GRAB(t) HOST.$0 | t -> HOST.($0 | t);
  nil;
}
bigraph { room:Room.(bag0:Bag[l] | t0:Token[l]) }

bigactor grabber hosted_at bag0 {
  observe(LINKED_TO(HOST));
  ready(obs);
  control(GRAB(t0));
}
