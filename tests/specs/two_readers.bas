# a and b each look at their bag; c grabs t0 meanwhile.  Under Def 3.13 read strictly
# (`atomic-rw = strict`), c may not act while a's or b's read-write window is open.
system two_readers;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room:Room.(bag0:Bag | bag1:Bag | t0:Token) }
locality HOST, CHILDREN(PARENT(HOST));

bigactor a hosted_at bag0 { observe(HOST); ready(x); }
bigactor b hosted_at bag1 { observe(HOST); ready(x); }
bigactor c hosted_at bag0 { control(GRAB(t0)); }
