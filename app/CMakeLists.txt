# The rockfrac executable.
