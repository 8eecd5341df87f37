# Back-channelling through HOSTED_AT: a changes no node — it has no rule, so its
# reachable area of influence Â_a is empty and Theorem 3.1's hypothesis holds — but its
# migration changes what b observes with HOSTED_AT, which §3.5's "one can modify …
# and the other can observe such modification" counts.
system thm3_1_hosted_at;
model {
  %active Room : 0; %active Bot : 1; %name w; %name lan;
  r0:Room.b0:Bot[w] | r1:Room.(b1:Bot[w] | b2:Bot[lan]);
}

bigactor a hosted_at b0 { migrate(b1); }
bigactor b hosted_at b2 { observe(HOSTED_AT(CHILDREN(PARENT(HOST)))); ready(x); }
