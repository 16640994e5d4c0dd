,obot: robots/mrm3_visco 1.0e!4
initial_ 2.0e-dq
