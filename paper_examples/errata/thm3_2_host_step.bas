# A single feedback bigActor whose ready(seen) may take, instead of its observation, the
# message it sent itself (⟨rcv⟩ takes any ⟨a ⇐ v⟩ of μ): its next host-language step,
# nodes(seen), then has no E' and no rule applies — unsafe (Def 3.10) within every
# hypothesis of Theorem 3.2.  The proof says "fun, and term are internal to the actor
# and can not generate a transition to an unsafe configuration": it assumes the host
# language total, which the thesis never states.
system thm3_2_host_step;
model {
  %active Room : 0; %active Bot : 1; %name w;
  r0:Room.b0:Bot[w];
}

bigactor me hosted_at b0 {
  observe(HOST);
  ready(seen);
  send(me, 1);
  observe(HOST);
  ready(seen);
  n = size(nodes(seen));
}
