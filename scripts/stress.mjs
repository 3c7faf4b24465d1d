// `node scripts/stress.mjs`: every flow for 10,000 steps at its default step on generated examples
// (rust/decflow-kernels/tests/stress.rs; minutes, so not part of npm test).
import { RUST, must } from './lib.mjs';

await must('cargo', ['test', '--release', '-p', 'decflow-kernels', '--test', 'stress', '--', '--ignored', '--nocapture', '--test-threads', '1'], { cwd: RUST });
