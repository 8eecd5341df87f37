# A grabber that twice takes a token it sees beside its bag, in a room that starts with
# any of a family of tokens: 0 to 3 of them (t0, t1, t2), each loose in the room or
# already in the other bag.  The invariant says bag0 never holds two tokens; it breaks
# in every member with two tokens loose in the room (bigactor bmc … finds one at once).
system token_family;
model {
  %active Room : 0; %active Bag : 0; %active Token : 0;
  %rule GRAB(t) HOST.$0 | t -> HOST.($0 | t);
  room:Room.(bag0:Bag | bag1:Bag);
}
locality HOST, CHILDREN(PARENT(HOST));
family t: 0..3 Token in room, bag1;
invariant one_token_in_bag0 = size(nodes(observe(bag0, "CHILDREN(HOST)"), Token)) < 2;

bigactor grabber hosted_at bag0 {
  k = 0;
  while k < 2 {
    observe(CHILDREN(PARENT(HOST)));
    ready(seen);
    if !empty(nodes(seen, Token)) { control(GRAB(first(nodes(seen, Token)))); }
    k = k + 1;
  }
}
