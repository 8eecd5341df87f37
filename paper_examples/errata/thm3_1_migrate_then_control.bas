# Back-channelling by a reaction after a migration: at c0, Â_mover (Def 3.6: mover's
# rule PACK from its host b1, by its rules alone) is {b1, box} and Ô_watcher (Def 3.8:
# the children of b0) is empty, so Theorem 3.1's hypothesis holds.  mover migrates to
# b0 and packs the box there: what watcher observes with CHILDREN(HOST) changes, by a
# ⟨ctr⟩ — a modification of the bigraph, as §3.5 words it.  Def 3.6's reachable area
# follows a bigActor's rules but not its migrations.
system thm3_1_migrate_then_control;
model {
  %active Room : 0; %active Bot : 1; %active Box : 0; %name w;
  %rule PACK HOST.$0 | Box -> HOST.($0 | Box);
  r0:Room.(b0:Bot[w] | b1:Bot[w] | box:Box);
}

bigactor watcher hosted_at b0 { observe(CHILDREN(HOST)); ready(seen); }
bigactor mover hosted_at b1 { migrate(b0); control(PACK); }
