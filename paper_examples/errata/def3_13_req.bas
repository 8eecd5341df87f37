# Def 3.13 lists req among Λθ, the labels no other bigActor may take inside a's window
# from its ⟨obs⟩ to its next ⟨ctr⟩/⟨mgrt⟩/⟨snd⟩; the prose below it lists only ctr, mgrt
# and snd (D10).  Here maker observes and then makes a box, while watcher only requests
# observations: some execution has watcher's ⟨req⟩ inside maker's window, which breaks
# atomicity with req in Λθ and not under the prose, which the checker follows.
system def3_13_req;
model {
  %active Room : 0; %active Bot : 1; %active Box : 0; %name w;
  %rule MAKE HOST.$0 -> HOST.($0 | Box);
  r0:Room.(b0:Bot[w] | b1:Bot[w]);
}
locality HOST;

bigactor maker hosted_at b0 { observe(HOST); ready(seen); control(MAKE); }
bigactor watcher hosted_at b1 { observe(CHILDREN(PARENT(HOST))); ready(seen); }
