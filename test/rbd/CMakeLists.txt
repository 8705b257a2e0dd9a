concord_add_test(test_rbd_vs_mujoco SOURCES test_rbd_vs_mujoco.cpp LIBS concord_rbd concord::mujoco)
concord_add_test(test_rbd_model SOURCES test_rbd_model.cpp LIBS concord_rbd)
concord_add_test(test_rbd_derivatives SOURCES test_rbd_derivatives.cpp LIBS concord_rbd)
concord_add_test(test_rbd_lie SOURCES test_lie.cpp LIBS concord_rbd)
