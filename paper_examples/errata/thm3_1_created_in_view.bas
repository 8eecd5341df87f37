# Back-channelling by a node created where another bigActor looks: maker's rule MAKE
# matches its host b0 and an empty room, r1, so Â_maker (Def 3.6) is {b0, r1}; watcher,
# hosted at r1, observes CHILDREN(HOST), whose nodes (Def 3.7: the nodes of [[q]]) are
# none, so Ô_watcher is empty and Theorem 3.1's hypothesis holds.  MAKE creates a box
# in r1, and what watcher observes changes: Def 3.7 leaves out the node whose children
# a query observes (docs/ERRATA.md E14).
system thm3_1_created_in_view;
model {
  %active Room : 0; %active Bot : 0; %active Box : 0;
  %rule MAKE HOST || Room -> HOST || Room.Box;
  r0:Room.b0:Bot | r1:Room;
}

bigactor maker hosted_at b0 { control(MAKE); }
bigactor watcher hosted_at r1 { observe(CHILDREN(HOST)); ready(seen); }
