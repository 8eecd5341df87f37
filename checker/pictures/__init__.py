"""Pictures: bigraphs and configurations in DOT as the thesis draws them, laid out by
Graphviz, and traces as self-contained HTML pages."""
