# b sends a two messages; a reads the first and, if it is 1, observes and asks to send
# itself 5; either way it then observes, and forgets what it read.  Both paths end in
# the same configuration, a's last ⟨obs⟩ the same; they differ only in whether a had
# made a request before that ⟨obs⟩ (Def 3.12 (1) or (2)), which it had on the first.
system recheck;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room:Room.bag0:Bag }

bigactor a hosted_at bag0 {
  ready(m);
  ready(n);
  if m == 1 {
    observe(HOST);
    ready(o);
    send(self, 5);
    ready(z);
  }
  observe(HOST);
  ready(o);
  o = 0; m = 0; n = 0; z = 0;
}

# b, who sends a 1 then a 2, is added by tests/test_feedback_cases.py (SENDER)
