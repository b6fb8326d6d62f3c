# The default controller of The Virtual Stuntman, §4.1: active when no other controller bids. It
# never bids itself, so it has no conditions; only its parameters.
description: moderate upright stance with loose arms, or a relaxed pose when lying (§4.1)
params:
  lying_slant: 0.8         # rad from vertical: beyond it the character is lying (v^u_y < 0.7)
  upright_stiffness: 0.6   # × the model's gains: "moderate force"
  arm_stiffness: 0.1       # "keeping the arms loose"
  lying_stiffness: 0.1     # "a relaxed pose"
  relaxed_pose: {knee: 0.3, thigh: -0.3, elbow: 0.4}
