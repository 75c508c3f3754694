# Tests of self- and body-body contact (issue 31) against answers known in
# advance (check.py); the primitives' distances, barrier and CCD are in
# unit/self_contact.
check_tests(PREFIX check_ DATA ${CMAKE_CURRENT_SOURCE_DIR}
  CHECKS pressed collide thin driven balls slide restart refusals
         surface_rest surface_press surface_blade surface_friction
         surface_refusals pile coil
  PARALLEL pressed collide balls slide surface_rest surface_blade pile coil)

label_tests()
