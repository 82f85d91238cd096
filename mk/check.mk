# check.mk: the tests' deep tier, beyond make test (which stays under 3 CPU minutes: README.md).
# A test program runs its make test tier with no option; here it runs its deeper ones (each
# program's opening comment says what each tier runs and why).
#   make check-deep   every deep sweep but the whole Jacobian products: the stratified sets of
#                     test_nd_jacobian, test_scheme_jacobian and test_solid_jacobian (192 cases,
#                     about 65 s), every scheme class of
#                     test_scheme_growth, the counts quoted in docs/theory.md 10.4 (the remedies'
#                     tests in full, through test_remedy_docs.sh --full), the full tier of each
#                     test whose make test tier is a subset, and test_batch with the library
#                     built by clang (tests/clang_paths.sh); .ci/run runs it after make test
#   make check-full   check-deep and the whole products: test_nd_jacobian --full (11520 cases, about
#                     2000 s of CPU time), test_scheme_jacobian --full (its chain part about 150 s,
#                     its lattice part, 3600 cases of up to 4000 particles, hours) and
#                     test_solid_jacobian --full (the solid's 7680 cases, one wave each: about 45 min
#                     of CPU time by the stratified tier's rate; not yet run whole)
# Both end with tests/run.sh's "N passed, N failed".  The longest runs come first, so that the
# two workers of tests/run.sh finish together: CHECK_DEEP is in the order of their CPU times
# (/usr/bin/time of each, 24 Dec 2026: test_general_roots --full 415 s, test_scheme_jacobian
# --stratified 192 s, test_scheme_growth --full 100 s, test_small_eig --full 62 s, ... down to
# test_eos_units --full 0.1 s; about 1020 s in all).

CHECK_DEEP := '$(B)/tests/test_general_roots --full' \
              '$(B)/tests/test_scheme_jacobian --stratified' \
              '$(B)/tests/test_scheme_growth --full' \
              '$(B)/tests/test_small_eig --full' \
              '$(B)/tests/test_replan_state --full' \
              '$(B)/tests/test_long_wave_band --full' \
              '$(B)/tests/test_solid_jacobian --stratified' \
              'tests/test_remedy_docs.sh --full' \
              '$(B)/tests/test_nd_jacobian --stratified' \
              '$(B)/tests/test_nd_dehnen_aly --full' \
              '$(B)/tests/test_viscous_dtlimit --full' \
              '$(B)/tests/test_nd_analysis --full' \
              '$(B)/tests/test_viscous_flutter --full' \
              '$(B)/tests/test_sim_scales --full' \
              'tests/test_solid_docs.sh --full' \
              '$(B)/tests/test_plan_validation --full' \
              '$(B)/tests/test_edges_analysis --full' \
              '$(B)/tests/test_stress --full' \
              '$(B)/tests/test_scale --full' \
              '$(B)/tests/test_analysis --full' \
              '$(B)/tests/test_map_format --full' \
              '$(B)/tests/test_rate_zero --full' \
              '$(B)/tests/test_qep --full' \
              'tests/test_map_nd.sh --full' \
              '$(B)/tests/test_solid --full' \
              '$(B)/tests/test_solid_band --full' \
              'tests/clang_paths.sh' \
              '$(B)/tests/test_eos_units --full'
CHECK_WHOLE := '$(B)/tests/test_scheme_jacobian --full --nd' '$(B)/tests/test_nd_jacobian --full' \
               '$(B)/tests/test_solid_jacobian --full' '$(B)/tests/test_scheme_jacobian --full --1d'

# What they run: the programs named, and those test_remedy_docs.sh --full runs.
CHECK_PROGS = $(sort $(filter $(B)/%,$(subst ',,$(CHECK_DEEP) $(CHECK_WHOLE))) \
                $(foreach t,'' _generic _nd _vectors,$(B)/tests/test_remedies$(subst ',,$(t))))

.PHONY: check-deep check-full check-against-020

check-deep: $(CHECK_PROGS) $(B)/examples/remedy_figdata $(B)/examples/seed2d $(B)/sphstab-map
	@B=$(B) sh tests/run.sh $(CHECK_DEEP)

check-full: $(CHECK_PROGS) $(B)/examples/remedy_figdata $(B)/sphstab-map
	@B=$(B) sh tests/run.sh $(CHECK_WHOLE) $(CHECK_DEEP)

# make check-against-020: a demonstration, not a test (neither make test nor .ci/run runs it): issue
# 21's reliability tests of this tree, built against release 0.2.0 (commit 77cc7f0, from this
# clone's history) and run there, where each must fail; it prints each test's failed checks and
# exits non-zero if one passes on 0.2.0 (tests/against020.sh says how each is built).
check-against-020:
	@CC='$(CC)' sh tests/against020.sh
