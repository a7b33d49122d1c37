# The t2r command line.
