# One bag among forty tokens and a rule with three parameters: the areas of influence at
# c0 (Def 3.5) try every triple of nodes — seconds of work before any step, which the
# time bound must cover (Theorem 3.4's partitioning at c0).
system forty_tokens;
model {
  %active Room : 0; %active Bag : 0; %active Token : 0;
  %rule GRAB3(x, y, z) HOST | x | y | z -> HOST.(x | y | z);
  nil;
}
bigraph { room:Room.(bag0:Bag | t0:Token | t1:Token | t2:Token | t3:Token | t4:Token | t5:Token | t6:Token | t7:Token | t8:Token | t9:Token | t10:Token | t11:Token | t12:Token | t13:Token | t14:Token | t15:Token | t16:Token | t17:Token | t18:Token | t19:Token | t20:Token | t21:Token | t22:Token | t23:Token | t24:Token | t25:Token | t26:Token | t27:Token | t28:Token | t29:Token | t30:Token | t31:Token | t32:Token | t33:Token | t34:Token | t35:Token | t36:Token | t37:Token | t38:Token | t39:Token) }

bigactor grabber hosted_at bag0 {
  observe(CHILDREN(PARENT(HOST)));
  ready(obs);
  if false { control(GRAB3(t0, t1, t2)); }
}
