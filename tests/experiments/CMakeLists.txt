# Outcome checks of the paper's experiments (check.py): each runs a file of
# parameter_files/experiments/ and checks the paper's claim.
check_tests(DATA ${CMAKE_SOURCE_DIR}/parameter_files/experiments
  CHECKS fig1 fig2 fig3 fig6 fig7 study collapse_3d)

label_tests()
