// A particle's state in the particles state buffer (std430, 32 bytes): its place on the wrap
// volume's torus, [0, L)^3 in true-world metres modulo L, the age of its current phase, its
// velocity and its phase (kFalling, or kLanded: snow settled, rain splashing).
struct Particle {
    vec4 placeAge;
    vec4 velocityPhase;
};
layout(std430, binding = 9) buffer ParticleState { Particle u_particles[]; };

const float kFalling = 0.0, kLanded = 1.0;

uniform float u_volume;      // L: the side of the cube around the camera the particles fill
uniform vec3 u_cameraWrap;   // the camera's true-world position modulo L (double on the CPU)
uniform vec3 u_drawEye;      // the camera in the shaders' world (zero when camera-relative)

// The particle's image nearest the camera: its offset from the eye, in [-L/2, L/2)^3.
vec3 offsetFromEye(vec3 place) { return mod(place - u_cameraWrap + 0.5 * u_volume, u_volume) - 0.5 * u_volume; }
