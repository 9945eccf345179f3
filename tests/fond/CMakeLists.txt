tino_add_test(test_fond
  SOURCES test_fond_pddl.cpp test_fond_refusals.cpp test_fond_policies.cpp test_fond_families.cpp pddl_interpreter.cpp pddl_grounder.cpp fond_solver.cpp prp_subset.cpp main.cpp
  LIBS tino_fond tino_driver tino_planner tino_bench_generator
  LABELS compiler fond)
