"""Configurations, bigraphs, labels and the changes a step makes, as people read them."""
