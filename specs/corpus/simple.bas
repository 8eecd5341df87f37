# The original runtime's *Simple* program, over its simple.bgm (corpus README):
# u1 observes the children of its parent in a loop; u0 observes, sends u1 a greeting
# (delivered: both on network), moves from l0 to l1, migrates to u1 and observes its
# host.  Final bigraph: l0.u1 | l1.u0.
system simple;
model "../../tests/corpus/bars-scala/simple.bgm";
rules bars;

bigactor watcher hosted_at u1 {
  loop {
    observe(CHILDREN(PARENT(HOST)));
    ready(view);
  }
}

bigactor mover hosted_at u0 {
  observe(CHILDREN(PARENT(HOST)));
  ready(view);
  send(watcher, "hello");
  control(MOVE_HOST_TO(l1));
  migrate(u1);
  observe(HOST);
  ready(me);
}
