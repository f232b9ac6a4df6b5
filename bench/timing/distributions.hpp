#pragma once
// The normal and Student t distributions, for the gate's intervals and p-values: no tables, any
// level. Pure; accurate to about 1e-10 in the range the gate uses (df >= 1, |t| < 1e6).
namespace texbench {

double normalCdf(double z);
double normalQuantile(double p);  // p in (0, 1)

double studentTCdf(double t, double df);       // P(T <= t), df > 0
double studentTQuantile(double p, double df);  // p in (0, 1), df > 0

}  // namespace texbench
