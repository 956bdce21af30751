// Index and orientation conventions used everywhere in voxface (cf. Kaldi's transition-model.h).
//
// Frames      0-based. Video frame t is centred on time t / fps seconds (fps a rational, e.g.
//             30000/1001). Audio analysis frame k covers samples [k*hop, k*hop + window).
// States      0-based ids 0..N-1 within one HMM; trimming renumbers the survivors in their old
//             order, so ids stay dense.
// Transitions A(i, j) = P(s_{t+1} = j | s_t = i): ROW-stochastic, rows sum to 1 (unlike mlpack).
// Initial     pi(i) = P(s_0 = i).
// Data        A sequence is an Eigen matrix with one ROW per frame and one column per dimension
//             (T x D, row-major in meaning: X.row(t) is frame t). Several sequences are held as a
//             std::vector of such matrices; statistics are summed over them.
// Face vector y_t stacks the registered point coordinates [x_0, y_0, x_1, y_1, ...] or their PCA
//             coefficients; the facial HMM observes [y_t, y_t - y_{t-1}] (position then velocity,
//             TR-98-20 eq. 3); frame 0 has no velocity and uses the position marginal only.
// Points      0-based, in the order of the template's name list; image coordinates in pixels with
//             the origin at the top-left pixel's centre, x to the right, y down.
// Logs        natural logs internally. Any reported entropy says its unit: *_bits or *_nats.
#pragma once
