# A world and no bigActor at all: α = ∅ at c0.
system nobody;
model "../../paper_examples/fig3_20_tokens.bgm";
bigraph { room:Room.bag0:Bag }
