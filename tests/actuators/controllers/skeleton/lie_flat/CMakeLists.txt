stuntman_add_controller_scenario(NAME lie_flat PLUGINS stuntman_push stuntman_controller_skeleton_fall stuntman_controller_pose
                                 stuntman_controller_skeleton_prone_to_crouch stuntman_controller_crouch_to_stand)
