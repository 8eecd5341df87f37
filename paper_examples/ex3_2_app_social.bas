# Example 3.2 (Figs 3.7, 3.8): the plain actor semantics of Fig 3.6.  app sends a status
# update to social, which keeps a map of statuses.
system ex3_2_app_social;
semantics actor;

actor app {
  send(social, ("Nina", "Feeling good"));
}

actor social with statusMap = {"Nina": "Put a spell on you", "Miles": "Kind of Blue"} {
  ready(x);
  statusMap = put(statusMap, x[0], x[1]);
}
