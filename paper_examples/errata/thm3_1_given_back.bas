# Back-channelling through a node another bigActor brought within reach: at c0 the box
# is in b1, so a's rule GIVE (a box from its host to another Bot) has no occurrence from
# a's host b0 by a's rules alone: Â_a (Def 3.6) is empty, and Theorem 3.1's hypothesis
# holds (a observes nothing).  b gives the box to b0; a gives it back; what b observes
# with CHILDREN(HOST) changes by a's ⟨ctr⟩.  Defs 3.6 and 3.8 follow one bigActor's
# rules, while the bigraph changes by everyone's (docs/ERRATA.md E13).
system thm3_1_given_back;
model {
  %active Room : 0; %active Bot : 0; %active Box : 0;
  %rule GIVE HOST.(Box | $0) | Bot.$1 -> HOST.$0 | Bot.($1 | Box);
  r0:Room.(b0:Bot | b1:Bot.box:Box);
}

bigactor a hosted_at b0 { control(GIVE); }
bigactor b hosted_at b1 { control(GIVE); observe(CHILDREN(HOST)); ready(seen); }
