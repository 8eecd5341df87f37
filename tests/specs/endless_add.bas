# a adds a token to its bag, and may again and again: every ⟨ctr⟩ gives a new bigraph,
# so the bigraphs a's rules reach (Def 3.6) are never all found.  b only looks at its
# own bag: what it can reach is found at once (Def 3.8).
system endless_add;
model {
  %active Room : 0; %active Bag : 0; %active Tok : 0;
  %rule ADD HOST.$0 -> HOST.($0 | Tok);
  nil;
}
bigraph { room:Room.(b0:Bag | b2:Bag) }

bigactor a hosted_at b0 { control(ADD); }
bigactor b hosted_at b2 { observe(HOST); ready(x); }
