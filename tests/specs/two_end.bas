# Two bigActors at c0; a ends at once, b waits for a message that never comes.
system two_end;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | bag1:Bag) }

bigactor a hosted_at bag0 { nil; }
bigactor b hosted_at bag1 { ready(m); }
