<!DOCTYPE module SYSTEM "module.dtd">

<module name="smc_motor_mixing" dir="actuators" task="actuators">
  <doc>
    <description>
      The paper's quadrotor mixer (minimum-thrust collective, Eqs. 36-38 of
      "Robust Attitude Control for Quadrotors with External Disturbances",
      docs/spec/CONTROL_SPEC.md section 5) as a replacement for motor_mixing.
      It turns COMMAND_ROLL/PITCH/YAW back into the torques u2..u4 (inverse
      of the scaling of stabilization_smc: u = cmd / MAX_PPRZ * U_MAX), takes
      the collective from COMMAND_THRUST (flight mode, full scale THRUST_FULL)
      or as the least that keeps every rotor at T_MIN (test-bed mode),
      desaturates (collective first, then yaw, then roll and pitch together),
      and writes one command per motor in [0, MAX_PPRZ], linear in the rotor
      speed (or the thrust). Motors off: every command is STOP_MOTOR.
      It hands the motor commands to Paparazzi in actuators_pprz[], servo
      order (SERVO_* below map the rotors to the servos), the way Paparazzi
      expects a controller with per-actuator outputs to do: the servos are set
      from it in the command_laws, and NPS (NPS_NO_MOTOR_MIXING) feeds it to
      the flight dynamics:
        call fun="smc_motor_mixing_run(autopilot_get_motors_on(),values)"
        set servo="TOP_LEFT" value="actuators_pprz[SERVO_TOP_LEFT_IDX]"
      (rotor order in smc_motor_mixing.commands[]: SMC_MOTOR_REAR_LEFT,
      SMC_MOTOR_REAR_RIGHT, SMC_MOTOR_FRONT_RIGHT, SMC_MOTOR_FRONT_LEFT;
      rear-left and front-right spin counter-clockwise seen from above, the
      others clockwise: the ardrone2 layout).
      Telemetry: MOTOR_MIXING (per-motor commands) and the module's own
      SMC_MIXER (conf/messages/smc_messages.xml: desaturation flags, motors
      on, thrusts, achieved u1..u4, Omr, motor commands, saturation and safe
      counters).
      It also provides the rotor-speed estimate Omr that stabilization_smc
      uses in the gyroscopic terms and the torques it realised (the observer
      laws' actuator feedback). Data flows one way: stabilization_smc reads
      both and pushes its safe request in (smc_motor_mixing_set_safe); this
      module reads nothing of the stabilization. The rotor and torque-scaling values are
      shared with stabilization_smc (section STABILIZATION_SMC).
    </description>
    <section name="SMC_MOTOR_MIXING" prefix="SMC_MOTOR_MIXING_">
      <define name="MAP_THRUST" value="0" unit="bool" description="0: motor command linear in rotor speed Omega_i; 1: linear in thrust T_i"/>
      <define name="T_FULL" value="2.5" unit="N" description="rotor thrust at motor command MAX_PPRZ; default STABILIZATION_SMC_T_MAX"/>
      <define name="THRUST_FULL" value="10.0" unit="N" description="collective u1 at COMMAND_THRUST = MAX_PPRZ (flight mode); default 4 STABILIZATION_SMC_T_MAX"/>
      <define name="FAILSAFE_THRUST" value="0.384" unit="N" description="collective of the safe command in flight mode (test bed: every rotor at T_MIN); default 4 STABILIZATION_SMC_T_MIN, which suits the rig only: set it (a little under hover) before free flight"/>
      <define name="STOP_MOTOR" value="-MAX_PPRZ" description="motor command when the motors are off"/>
      <define name="SERVO_REAR_LEFT" value="0" description="servo index (SERVO_name_IDX of the airframe) of rotor 1: the mixer writes actuators_pprz[] in servo order; ardrone2: SERVO_BOTTOM_LEFT_IDX"/>
      <define name="SERVO_REAR_RIGHT" value="1" description="servo index of rotor 2; ardrone2: SERVO_BOTTOM_RIGHT_IDX"/>
      <define name="SERVO_FRONT_RIGHT" value="2" description="servo index of rotor 3; ardrone2: SERVO_TOP_RIGHT_IDX"/>
      <define name="SERVO_FRONT_LEFT" value="3" description="servo index of rotor 4; ardrone2: SERVO_TOP_LEFT_IDX"/>
    </section>
    <section name="STABILIZATION_SMC" prefix="STABILIZATION_SMC_">
      <define name="TESTBED" value="1" unit="bool" description="1: test-bed collective (Eq. 38), 0: collective from COMMAND_THRUST"/>
      <define name="ARM" value="0.18" unit="m" description="rotor arm L"/>
      <define name="KT" value="5.7e-6" unit="N s^2" description="thrust coefficient"/>
      <define name="KM" value="1.7e-7" unit="N m s^2" description="drag-torque coefficient"/>
      <define name="T_MIN" value="0.096" unit="N" description="minimum rotor thrust"/>
      <define name="T_MAX" value="2.5" unit="N" description="maximum rotor thrust"/>
      <define name="U_MAX_ROLL" value="0.6119" unit="N m" description="roll torque at |COMMAND_ROLL| = MAX_PPRZ; default (sqrt2/2) ARM 2 (T_MAX - T_MIN)"/>
      <define name="U_MAX_PITCH" value="0.6119" unit="N m" description="pitch torque at |COMMAND_PITCH| = MAX_PPRZ; default (sqrt2/2) ARM 2 (T_MAX - T_MIN)"/>
      <define name="U_MAX_YAW" value="0.1434" unit="N m" description="yaw torque at |COMMAND_YAW| = MAX_PPRZ; default (KM/KT) 2 (T_MAX - T_MIN)"/>
    </section>
  </doc>
  <dep>
    <depends>@commands,stabilization_smc</depends>
    <conflicts>motor_mixing</conflicts>
    <provides>mixing</provides>
  </dep>
  <header>
    <file name="smc_motor_mixing.h"/>
  </header>
  <init fun="smc_motor_mixing_init()"/>
  <makefile target="ap|nps">
    <!-- the core mixer (smc_mixer.c) comes with stabilization_smc -->
    <define name="USE_SMC_MOTOR_MIXING"/>
    <file name="smc_motor_mixing.c"/>
  </makefile>
</module>
