# White-box tests of lib/ internals (owned by the core developer).
