function [cost, feasible, winner, nFeasible, nextState] = frenet_planner( ...
    s0, v0, a0, d0, dd0, ddd0, nD, knots, coef, obstacles, ...
    R_ROBOT, V_MAX, A_MAX, K_MAX, K_J, K_T, K_D, K_LAT, K_LON, V_REF) %#codegen
% FRENET_PLANNER  One planning cycle of the FOT-4000 Frenet-frame planner
% (frenet_case/../shared/design/frenet_spec.md), the MATLAB Function block
% "Planner/frenet_planner" of the FrenetPlanner Simulink model.
%
% Inputs (signals): the Frenet state s0, v0, a0, d0, dd0, ddd0 and nD, the
% number of lateral offsets (40 + 10*m, spec 2.8; at most 4000).
% Inputs (tunable block parameters): the reference-path spline (knots 13x1,
% coef 12x8 = [ax bx cx ex ay by cy ey] per segment, computed once on the
% host), obstacles 8x3 = [x y r], and the limits and weights.
% Outputs: cost and feasible per candidate (variable size, at most
% 400,000), the 1-based winner index (0: no feasible candidate), the number
% of feasible candidates and the next state (the winner at t = dt).
%
% Structured for retargeting (the study's lesson 1): all the work sits in
% ONE candidate-wise loop whose iterations are independent; each iteration
% keeps its samples in fixed-size local arrays (at most 26 samples), so GPU
% Coder maps it to one thread per candidate with thread-private scratch and
% no per-sample arrays in global memory. Inside it the cheap checks come
% first: the kinematic pass (polynomials only) rejects most candidates
% before the Cartesian pass (atan2/sin/cos per sample) and the curvature
% pass run, and each pass stops at its first violation. The feasibility
% mask and the feasible costs are those of evaluating every check; the cost
% of an infeasible candidate is not defined (partial sums).

coder.gpu.kernelfun;

DT = 0.25;
N_T = 10;
N_V = 10;
N_MAX = 26;
nCand = nD * N_T * N_V;

coder.varsize('cost', [400000 1], [1 0]);
coder.varsize('feasible', [400000 1], [1 0]);
cost = coder.nullcopy(zeros(nCand, 1));
feasible = coder.nullcopy(false(nCand, 1));

% Collision threshold per obstacle, compared against squared distances.
obsR2 = (obstacles(:, 3) + R_ROBOT) .^ 2;

% Lateral grid: d_i = dMin + 0.25*i, from the integer index (spec 2.1, 2.8).
dMin = -5.0 - 1.25 * ((nD - 40) / 10);

coder.gpu.kernel;
for c = 1:nCand
    S = coder.nullcopy(zeros(N_MAX, 1));
    Dl = coder.nullcopy(zeros(N_MAX, 1));
    X = coder.nullcopy(zeros(N_MAX, 1));
    Y = coder.nullcopy(zeros(N_MAX, 1));

    % Candidate c-1 = (iD*N_T + iT)*N_V + iV: lateral offset outermost.
    ci = int32(c - 1);
    iD = idivide(ci, int32(100));
    iT = idivide(ci, int32(10)) - iD * 10;
    iV = ci - idivide(ci, int32(10)) * 10;
    D = dMin + 0.25 * double(iD);
    T = double(iT + 16) * DT;
    V = V_REF + double(iV - 5);
    N = iT + 17;

    % Lateral quintic, closed form of the end-condition system (no mldivide).
    a2 = ddd0 / 2;
    T2 = T * T;
    T3 = T2 * T;
    h = D - ((d0 + dd0 * T) + a2 * T2);
    h1 = -(dd0 + 2 * a2 * T);
    h2 = -2 * a2;
    a3 = ((10 * h - 4 * h1 * T) + 0.5 * h2 * T2) / T3;
    a4 = ((-15 * h + 7 * h1 * T) - h2 * T2) / (T3 * T);
    a5 = ((6 * h - 3 * h1 * T) + 0.5 * h2 * T2) / (T3 * T * T);

    % Longitudinal quartic (velocity keeping).
    b2 = a0 / 2;
    g1 = (V - v0) - 2 * b2 * T;
    g2 = -2 * b2;
    b3 = g1 / T2 - g2 / (3 * T);
    b4 = -g1 / (2 * T3) + g2 / (4 * T2);

    % Pass 1, kinematics only (cheap polynomials): speed, acceleration and
    % off-path limits, jerk sums. Stops at the first violation.
    ok = true;
    Jp = 0;
    Js = 0;
    dEnd = 0;
    sdEnd = 0;
    for n = 1:N
        t = double(n - 1) * DT;
        d = d0 + t * (dd0 + t * (a2 + t * (a3 + t * (a4 + t * a5))));
        d3 = 6 * a3 + t * (24 * a4 + t * (60 * a5));
        s = s0 + t * (v0 + t * (b2 + t * (b3 + t * b4)));
        sd = v0 + t * (2 * b2 + t * (3 * b3 + t * (4 * b4)));
        sdd = 2 * b2 + t * (6 * b3 + t * (12 * b4));
        s3 = 6 * b3 + t * (24 * b4);
        Jp = Jp + d3 * d3;
        Js = Js + s3 * s3;
        dEnd = d;
        sdEnd = sd;
        S(n) = s;
        Dl(n) = d;
        % beyond the last knot is off-path
        if sd > V_MAX || abs(sdd) > A_MAX || s > knots(13)
            ok = false;
            break;
        end
    end

    % Pass 2, Cartesian samples and collisions, only for kinematically
    % feasible candidates; the samples after the first collision are skipped
    % (a guarded body rather than a break: GPU Coder then emits a counted
    % loop, which the OpenCL compilers optimise better than the exit-flag
    % while loop a break becomes).
    if ok
        for n = 1:N
            if ok
                % Segment lookup: the largest m with knots(m) <= s (bisect
                % right), clamped to the 12 segments.
                lo = int32(0);
                hi = int32(13);
                while lo < hi
                    mid = idivide(lo + hi, int32(2));
                    if S(n) < knots(mid + 1)
                        hi = mid;
                    else
                        lo = mid + 1;
                    end
                end
                m = min(max(lo - 1, int32(0)), int32(11)) + 1;

                u = S(n) - knots(m);
                xr = coef(m, 1) + u * (coef(m, 2) + u * (coef(m, 3) + u * coef(m, 4)));
                yr = coef(m, 5) + u * (coef(m, 6) + u * (coef(m, 7) + u * coef(m, 8)));
                dx = coef(m, 2) + u * (2 * coef(m, 3) + u * (3 * coef(m, 4)));
                dy = coef(m, 6) + u * (2 * coef(m, 7) + u * (3 * coef(m, 8)));
                psi = atan2(dy, dx);
                X(n) = xr - Dl(n) * sin(psi);
                Y(n) = yr + Dl(n) * cos(psi);
                for o = 1:8
                    ex = X(n) - obstacles(o, 1);
                    ey = Y(n) - obstacles(o, 2);
                    if ex * ex + ey * ey <= obsR2(o)
                        ok = false;
                    end
                end
            end
        end
    end

    % Pass 3, curvature from headings and arc lengths between consecutive
    % samples (theta(N) = theta(N-1)), heading difference wrapped into
    % (-pi, pi]. Only for candidates still feasible; stops at the first excess.
    if ok
        thetaPrev = atan2(Y(2) - Y(1), X(2) - X(1));
        dsPrev = hypot(X(2) - X(1), Y(2) - Y(1));
        for n = 2:N
            thetaN = thetaPrev;
            dsN = dsPrev;
            if n <= N - 1
                ex = X(n + 1) - X(n);
                ey = Y(n + 1) - Y(n);
                thetaN = atan2(ey, ex);
                dsN = hypot(ex, ey);
            end
            dth = thetaN - thetaPrev;
            while dth > pi
                dth = dth - 2 * pi;
            end
            while dth <= -pi
                dth = dth + 2 * pi;
            end
            if abs(dth / dsPrev) > K_MAX
                ok = false;
                break;
            end
            thetaPrev = thetaN;
            dsPrev = dsN;
        end
    end

    feasible(c) = ok;
    cost(c) = K_LAT * ((K_J * Jp + K_T * T) + K_D * (dEnd * dEnd)) + ...
              K_LON * ((K_J * Js + K_T * T) + K_D * ((V_REF - sdEnd) * (V_REF - sdEnd)));
end

% Selection: argmin over feasible candidates, ties to the smallest index
% (strict "<" in increasing c). A loop-carried scan: stays on the host.
winner = 0;
nFeasible = 0;
best = 0;
for c = 1:nCand
    if feasible(c)
        nFeasible = nFeasible + 1;
        if winner == 0 || cost(c) < best
            best = cost(c);
            winner = c;
        end
    end
end

% Next state: the winner's polynomials at t = dt.
nextState = [s0; v0; a0; d0; dd0; ddd0];
if winner > 0
    ci = int32(winner - 1);
    iD = idivide(ci, int32(100));
    iT = idivide(ci, int32(10)) - iD * 10;
    iV = ci - idivide(ci, int32(10)) * 10;
    D = dMin + 0.25 * double(iD);
    T = double(iT + 16) * DT;
    V = V_REF + double(iV - 5);
    a2 = ddd0 / 2;
    T2 = T * T;
    T3 = T2 * T;
    h = D - ((d0 + dd0 * T) + a2 * T2);
    h1 = -(dd0 + 2 * a2 * T);
    h2 = -2 * a2;
    a3 = ((10 * h - 4 * h1 * T) + 0.5 * h2 * T2) / T3;
    a4 = ((-15 * h + 7 * h1 * T) - h2 * T2) / (T3 * T);
    a5 = ((6 * h - 3 * h1 * T) + 0.5 * h2 * T2) / (T3 * T * T);
    b2 = a0 / 2;
    g1 = (V - v0) - 2 * b2 * T;
    g2 = -2 * b2;
    b3 = g1 / T2 - g2 / (3 * T);
    b4 = -g1 / (2 * T3) + g2 / (4 * T2);
    t = DT;
    nextState(1) = s0 + t * (v0 + t * (b2 + t * (b3 + t * b4)));
    nextState(2) = v0 + t * (2 * b2 + t * (3 * b3 + t * (4 * b4)));
    nextState(3) = 2 * b2 + t * (6 * b3 + t * (12 * b4));
    nextState(4) = d0 + t * (dd0 + t * (a2 + t * (a3 + t * (a4 + t * a5))));
    nextState(5) = dd0 + t * (2 * a2 + t * (3 * a3 + t * (4 * a4 + t * (5 * a5))));
    nextState(6) = 2 * a2 + t * (6 * a3 + t * (12 * a4 + t * (20 * a5)));
end
end
