"""``bigactor repl``: stepping a spec's configurations by hand."""
