# dpem::base: the general infrastructure every layer may use, the DP core included (it depends on
# the standard library alone): files written whole or not at all.
dpem_add_library(base NO_EIGEN)
