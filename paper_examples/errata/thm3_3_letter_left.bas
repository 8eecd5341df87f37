# A message to a bigActor that has ended: reader has nothing to do and ends; writer,
# feedback, observes its neighbourhood and sends reader a message, which joins μ (⟨snd⟩
# has no premise that the addressee is alive) and stays there.  Once writer ends too,
# α = ∅ but μ ≠ ∅: not terminal (Def 3.9), and no rule applies — unsafe, within every
# hypothesis of Theorems 3.3 and 3.4.  Their proofs reduce to Theorem 3.2, whose
# α_i = {a} for all i lets no bigActor end.
system thm3_3_letter_left;
model {
  %active Room : 0; %active Bot : 1; %name w;
  r0:Room.(b0:Bot[w] | b1:Bot[w]);
}

bigactor writer hosted_at b0 {
  observe(CHILDREN(PARENT(HOST)));
  ready(seen);
  send(reader, 1);
}
bigactor reader hosted_at b1 { }
