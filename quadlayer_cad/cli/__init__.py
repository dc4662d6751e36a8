"""The ``quadlayer`` command line: one module per subcommand."""
