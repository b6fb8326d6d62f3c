stuntman_add_controller_scenario(NAME skeleton_sequence PLUGINS stuntman_push stuntman_controller_skeleton_fall stuntman_controller_pose
                                 stuntman_controller_skeleton_prone_to_crouch stuntman_controller_crouch_to_stand)
