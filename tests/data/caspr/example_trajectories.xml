<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE trajectories SYSTEM "../../../../templates/trajectories.dtd">
<!-- Written for taut's tests in the structure CASPR's parser reads (JointTrajectory.m); the
     numbers are ours, for a SPATIAL_EULER_XYZ joint: q = [x y z a b g]. -->
<trajectories>
    <joint_trajectories>
        <linear_spline_trajectory id="line" time_definition="absolute" time_step="0.1">
            <points>
                <point><q>0 0 1 0 0 0</q></point>
                <point time="1.0"><q>0.5 0 1 0.1 0 0</q></point>
                <point time="1.5"><q>0.5 0.5 1.2 0.1 0.2 0</q></point>
            </points>
        </linear_spline_trajectory>
        <cubic_spline_trajectory id="cubic" time_definition="relative" time_step="0.05">
            <points>
                <point><q>0 0 1 0 0 0</q><q_dot>0 0 0 0 0 0</q_dot></point>
                <point time="1.0"><q>0.4 -0.2 1.1 0.1 -0.1 0.2</q><q_dot>0.2 0 0 0 0 0.1</q_dot></point>
                <point time="0.5"><q>0.5 0 1 0 0 0</q><q_dot>0 0 0 0 0 0</q_dot></point>
            </points>
        </cubic_spline_trajectory>
        <quintic_spline_trajectory id="quintic" time_definition="relative" time_step="0.01">
            <points>
                <point>
                    <q>-1 -0.5 1.5 0.2 -0.4 0.1</q>
                    <q_dot>0.0 0.0 0.0 0.0 0.0 0.0</q_dot>
                    <q_ddot>0.0 0.0 0.0 0.0 0.0 0.0</q_ddot>
                </point>
                <point time="1.0">
                    <q>1 0.5 0.5 0.3 0.0 -0.2</q>
                    <q_dot>0.0 0.0 0.0 0.0 0.0 0.0</q_dot>
                    <q_ddot>0.0 0.0 0.0 0.0 0.0 0.0</q_ddot>
                </point>
            </points>
        </quintic_spline_trajectory>
        <cubic_spline_average_velocity_trajectory id="average" time_definition="absolute" time_step="0.1">
            <points>
                <point><q>0 0 1 0 0 0</q><q_dot>0 0 0 0 0 0</q_dot></point>
                <point time="1.0"><q>1 0 1 0 0 0</q></point>
                <point time="3.0"><q>2 1 1 0 0 0.5</q></point>
                <point time="4.0"><q>2 1 2 0 0 0.5</q><q_dot>0 0 0 0 0 0</q_dot></point>
            </points>
        </cubic_spline_average_velocity_trajectory>
    </joint_trajectories>
</trajectories>
