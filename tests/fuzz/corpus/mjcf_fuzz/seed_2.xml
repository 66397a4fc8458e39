<mujoco><worldbody><body mocap="true" name="m"><geom type="sphere" size="0.05"/></body></worldbody><keyframe><key name="home" mpos="0 0 1"/></keyframe></mujoco>
