# A grabber that sees only its bag and grabs two tokens at once: under `feedback = whole`
# the request needs t0 and t1, neither of which the observation shows (Def 3.12 (3)).
system grab_two;
model {
  %active Room : 0; %active Bag : 0; %active Token : 0;
  %rule GRAB2(t, u) HOST.$0 | t | u -> HOST.($0 | t | u);
  nil;
}
bigraph { room:Room.(bag0:Bag | t0:Token | t1:Token) }

bigactor grabber hosted_at bag0 {
  observe(HOST);
  ready(obs);
  control(GRAB2(t0, t1));
}
